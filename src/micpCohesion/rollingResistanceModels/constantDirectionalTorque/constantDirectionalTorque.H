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
    Foam::rollingResistanceModels::constantDirectionalTorque

Group
    grpMicpCohesion

Description
    Constant directional torque (CDT) rolling resistance, LIGGGHTS
    'rolling_friction cdt' (rolling_model_cdt.h; Ai et al. 2011, model A):
    \f[
        T_{r,i} = -\mu_r R^* |F_n| \frac{\omega_r}{|\omega_r|}, \quad
        \omega_r = \omega_i - \omega_j
    \f]
    with the component along e_n (torsion) removed; T_{r,j} = -T_{r,i}.
    Its magnitude is capped at mu_r R* |F_n| by construction. F_n is the
    total normal force (cohesion included). Known limitation (Ai et al.
    2011): the torque does not vanish at rest and may make a grain
    oscillate; use epsd for static packings.

Usage
    \verbatim
    rollingResistanceModel  constantDirectionalTorque;
    \endverbatim
    mu_r: rollingFriction per material/pair (contactMaterials).

SourceFiles
    (header only; registered by contactLaw/contactLawModels.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef rollingResistanceModels_constantDirectionalTorque_H
#define rollingResistanceModels_constantDirectionalTorque_H

#include "rollingResistanceModel.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactStiffness.H"
#include "contactPairCoefficients.H"

registerContactLawModel(rollingResistance, constantDirectionalTorque)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace rollingResistanceModels
{

/*---------------------------------------------------------------------------*                   Class constantDirectionalTorque Declaration
\*---------------------------------------------------------------------------*/

class constantDirectionalTorque
:
    public rollingResistanceModel
{
public:

    //- The inline kernel
    struct kernel
    {
        //- Add the rolling torque
        inline void apply(applyKernelParameters) const
        {
            const vector wr(g.omegaI - g.omegaJ);
            const scalar wrMag = mag(wr);

            if (wrMag > VSMALL)
            {
                vector Tr
                (
                    -c.rollingFriction*g.effectiveRadius*mag(normalForce)
                   *wr/wrMag
                );
                Tr -= (Tr & g.normal)*g.normal;

                f.addRollingTorque(Tr);
            }
        }
    };


    //- Runtime type information
    TypeName("constantDirectionalTorque");


    // Constructors

        //- Construct from the contact law dictionary
        explicit constantDirectionalTorque(const dictionary&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rollingResistanceModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
