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
    Foam::contactEvaluator

Group
    grpMicpCohesion

Description
    A contact law behind one virtual call per contact: the abstract
    interface, and contactEvaluator::kernelEvaluator<Kernel> wrapping a
    contactKernel. For code that cannot be templated on the kernel and
    as the baseline of the benchmark (bench/micpCohesion): the inlined
    kernel through contactLaw::visit is the fast path.

SourceFiles
    contactEvaluator.H

\*---------------------------------------------------------------------------*/

#ifndef contactEvaluator_H
#define contactEvaluator_H

#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactPairCoefficients.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                       Class contactEvaluator Declaration
\*---------------------------------------------------------------------------*/

class contactEvaluator
{
public:

    //- The evaluator of one kernel type
    template<class Kernel>
    class kernelEvaluator;


    //- Destructor
    virtual ~contactEvaluator() = default;


    // Member Functions

        //- Evaluate one contact (see contactKernel::evaluate)
        virtual void evaluate
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const scalar deltaT,
            contactHistory& h,
            contactForce& f
        ) const = 0;
};


/*---------------------------------------------------------------------------*               Class contactEvaluator::kernelEvaluator Declaration
\*---------------------------------------------------------------------------*/

template<class Kernel>
class contactEvaluator::kernelEvaluator
:
    public contactEvaluator
{
    // Private Data

        const Kernel kernel_;


public:

    // Constructors

        //- Construct from a kernel
        explicit kernelEvaluator(const Kernel& kernel)
        :
            kernel_(kernel)
        {}


    // Member Functions

        //- Evaluate one contact
        virtual void evaluate
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const scalar deltaT,
            contactHistory& h,
            contactForce& f
        ) const
        {
            kernel_.evaluate(c, g, deltaT, h, f);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
