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
    Foam::fluidForce

Group
    grpDemCoupling

Description
    The run-time selectable fluidForceModel of a force Force (a
    fluidForcePhysics): the scaffolding every force model shares.
    - Its type name, the word of the force in 'forceModels', is the name of
      the class Force (makeFluidForce sets it), so class, folder, file and
      dictionary word are one name.
    - It gives Force the sub-dictionary <name>Coeffs of the coupling
      dictionary to read its coefficients from (the coupling dictionary
      itself if there is none).
    - add() adds Force's explicit force to F_e and its drag coefficient to
      K; exchangedWithFluid() is Force's.

Usage
    In the model's .C, inside namespace Foam:
    \verbatim
    makeFluidForce(diFeliceDrag);
    \endverbatim
    and one line in src/demCoupling/Make/files.

SourceFiles
    fluidForce.H

\*---------------------------------------------------------------------------*/

#ifndef fluidForce_H
#define fluidForce_H

#include "fluidForcePhysics.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fluidForce Declaration
\*---------------------------------------------------------------------------*/

template<class Force>
class fluidForce
:
    public fluidForceModel
{
    // Private Data

        //- The force, with its coefficients
        const Force force_;


public:

    //- Runtime type information: the name of Force (makeFluidForce)
    static const word typeName;

    //- Debug switch
    static int debug;

    //- The type name
    virtual const word& type() const
    {
        return typeName;
    }


    // Constructors

        //- Construct from the coupling dictionary and the fluid
        fluidForce(const dictionary& dict, const fluidProperties& fluid)
        :
            fluidForceModel(dict, fluid),
            force_(dict.optionalSubDict(typeName + "Coeffs"))
        {}


    //- Destructor
    virtual ~fluidForce() = default;


    // Member Functions

        //- The force, with its coefficients
        const Force& force() const
        {
            return force_;
        }

        //- Whether the reaction of this force enters the fluid's momentum
        //  exchange term
        virtual bool exchangedWithFluid() const
        {
            return Force::exchangedWithFluid;
        }

        //- Add this force on one grain: to the explicit force [N] and the
        //  drag coefficient K [kg/s]
        virtual void add
        (
            const grain& p,
            const fluidAtGrain& f,
            vector& explicitForce,
            scalar& dragCoeff
        ) const
        {
            explicitForce += force_.force(p, f, fluid_);
            dragCoeff += force_.dragCoeff(p, f, fluid_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Make the force Force selectable as the word Force in 'forceModels'
//  (use inside namespace Foam, in one .C)
#define makeFluidForce(Force)                                                  \
                                                                               \
    typedef fluidForce<Force> Force##FluidForce;                               \
    defineTemplateTypeNameAndDebugWithName(Force##FluidForce, #Force, 0);      \
    addToRunTimeSelectionTable(fluidForceModel, Force##FluidForce, dictionary)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
