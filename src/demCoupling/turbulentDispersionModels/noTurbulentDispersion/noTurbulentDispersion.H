/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::noTurbulentDispersion

Group
    grpDemCoupling

Description
    No turbulent fluctuation: the grains see the mean (RANS) fluid velocity,
    as CFDEMcoupling and the paper's simulations.

Usage
    \verbatim
    coupling
    {
        turbulentDispersion none;      // the default
    }
    \endverbatim

SourceFiles
    noTurbulentDispersion.C

\*---------------------------------------------------------------------------*/

#ifndef noTurbulentDispersion_H
#define noTurbulentDispersion_H

#include "turbulentDispersionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class noTurbulentDispersion Declaration
\*---------------------------------------------------------------------------*/

class noTurbulentDispersion
:
    public turbulentDispersionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the coupling dictionary
        explicit noTurbulentDispersion(const dictionary& dict);


    //- Destructor
    virtual ~noTurbulentDispersion() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual vector fluctuation
        (
            const label,
            const grainInTurbulence&,
            const scalar
        )
        {
            return Zero;
        }

        virtual void synchronise(const labelUList&, const labelUList&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
